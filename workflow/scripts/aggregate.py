"""Tables and plots of an ensemble from its members' `summary.json` and
`series.csv` (docs/scenes.md).

For every parameter point and quantity, over the `n` members whose value is
a finite number (`mu_asm` is `null` when the strain does not grow: such
members are counted apart, `n_null`):

- mean `m = (1/n) sum x_i`;
- standard deviation `s = sqrt(sum (x_i - m)^2 / (n - 1))` (none for n = 1);
- standard error of the mean `s / sqrt(n)`;
- spread: the smallest and largest `x_i`; and whether the paper's value lies
  in `[min, max]`.

With `single_seed`, the tables also give that seed's own value: the
single run the ensemble extends.

Quantities: the `summary.json` keys of the ensemble's `quantities` (and
`F_kBT_per_nm`, the whole assembly's free energy: `F_per_particle_kBT_per_nm`
times `particles`), and for
each time `T` of `times` the `series.csv` columns of `series` in the row
with `|t - T| <= 1e-6` ns (named `COLUMN@T`). The free-energy columns
(`F`, `F_hydrophobic`, `F_repulsion`, pN) are given per particle in
kBT/nm, the unit of `summary.json`'s `F_per_particle_kBT_per_nm`: scaled by
that value over `F` of the same summary (one factor, the runner's own);
with `free_energy: total`, for the whole assembly (times `particles`; the
vesicle's, about 30 kBT/nm in the paper). With `rupture: true` (a vesicle),
also `pore_max`, `ruptured` (0 or 1: its mean over the members is the
fraction that ruptures) and `t_rupture` (ns, `null` for an intact member)
of `rupture.py`, and below the table the rupture per point and, for an
ensemble varying one parameter, each seed's bracket of the threshold.

With `shape: true` (a vesicle), also the outline's Fourier amplitudes
`a2`, `a4`, the corner direction `psi4` and the `roundness` of `shape.py`
at the end of the run.

With `windows: [[t0, t1], ...]` (a shear), also `mu_asm[t0-t1]`: `mu_asm`
with the strain's slope fitted over that window only (`fit_window.py`).

The paper's value of a quantity is a number, or by point a mapping
`{POINT: value}` (a rupture at one rate and not at another).

Writes, in the report folder: `ENSEMBLE.csv` (one row per point and
quantity), `ENSEMBLE_members.csv` (one row per member), `ENSEMBLE_table.md`
(the table alone, spliced into docs/reproduction.md by
`include_tables.py`), `ENSEMBLE.md` (table, members, plots) and the plots
`img/ENSEMBLE.png` (each quantity against the points: the members, their
mean with its standard error, the spread, the paper's value) and `img/ENSEMBLE_series.png`
(each series column against `t`: every member, the mean and its standard
error).
"""

import csv
import json
import math
import statistics
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from fit_window import mu_asm, shear_of, window_name  # noqa: E402
from rupture import brackets, rupture  # noqa: E402
from shape import shape  # noqa: E402

FREE_ENERGY_COLUMNS = ("F", "F_hydrophobic", "F_repulsion")
TIME_TOLERANCE = 1e-6


def stats(values, paper=None):
    """Mean, standard deviation, standard error and spread of the finite
    numbers among `values` (`None` counted as `n_null`); whether `paper`
    lies in the spread."""
    finite = [v for v in values if v is not None and math.isfinite(v)]
    n = len(finite)
    out = {"n": n, "n_null": sum(v is None for v in values)}
    out["mean"] = statistics.fmean(finite) if n else None
    out["std"] = statistics.stdev(finite) if n > 1 else None
    out["sem"] = out["std"] / math.sqrt(n) if n > 1 else None
    out["min"] = min(finite) if n else None
    out["max"] = max(finite) if n else None
    out["paper"] = paper
    out["paper_inside"] = None if paper is None or not n else out["min"] <= paper <= out["max"]
    return out


def read_series(path):
    """`series.csv` as `{column: [float or None]}`."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no rows")
    return {k: [float(r[k]) if r[k] != "" else None for r in rows] for k in rows[0]}


def series_value(series, column, time, path):
    """The value of `column` in the row at `t = time`."""
    if column not in series:
        raise ValueError(f"{path}: no column {column!r}")
    for t, v in zip(series["t"], series[column]):
        if abs(t - time) <= TIME_TOLERANCE:
            return v
    raise ValueError(f"{path}: no row at t = {time} (last t = {series['t'][-1]})")


def free_energy_scale(summary, spec):
    """The factor from the runner's `F` (pN) to the table's unit: kBT/nm per
    particle, or for the whole assembly with `free_energy: total`
    (module doc), from the run's `summary`."""
    scale = summary["F_per_particle_kBT_per_nm"] / summary["F"]
    if spec.get("free_energy", "per_particle") == "total":
        scale *= summary["particles"]
    return scale


def scale_free_energy(series, scale):
    """Multiplies the free-energy columns of `series` by `scale` in place
    (missing values stay None)."""
    for column in FREE_ENERGY_COLUMNS:
        if column in series:
            series[column] = [v * scale if v is not None else None for v in series[column]]


def member_values(run_dir, spec):
    """A member's quantities: `(values, series)` from its run folder."""
    run_dir = Path(run_dir)
    summary = json.loads((run_dir / "summary.json").read_text())
    series = read_series(run_dir / "series.csv")
    scale = free_energy_scale(summary, spec)
    values = {}
    for key in spec.get("quantities", []):
        if key == "F_kBT_per_nm":
            values[key] = summary["F_per_particle_kBT_per_nm"] * summary["particles"]
            continue
        if key not in summary:
            raise ValueError(f"{run_dir}/summary.json: no key {key!r}")
        values[key] = summary[key]
    for time in spec.get("times", []):
        for column in spec.get("series", []):
            v = series_value(series, column, time, run_dir / "series.csv")
            if column in FREE_ENERGY_COLUMNS and v is not None:
                v *= scale
            values[f"{column}@{time:g}"] = v
    if spec.get("rupture"):
        values.update(rupture(run_dir))
    if spec.get("shape"):
        values.update(shape(run_dir))
    if spec.get("windows"):
        rate, mu = shear_of(run_dir)
        for w in spec["windows"]:
            values[window_name(w)] = mu_asm(series, rate, mu, *w)
    scale_free_energy(series, scale)
    return values, series


def aggregate(spec, members):
    """The ensemble's table: `members` is `[{point, params, seed, dir}]`; returns
    `(rows, member_rows, series)` with one row per point and quantity,
    one per member, and per point the members' series."""
    paper = spec.get("paper") or {}
    by_point, member_rows, series = {}, [], {}
    for m in members:
        values, s = member_values(m["dir"], spec)
        member_rows.append({"point": m["point"], "seed": m["seed"], **m["params"], **values})
        by_point.setdefault(m["point"], (m["params"], []))[1].append(values)
        series.setdefault(m["point"], []).append(s)
    rows = []
    single = spec.get("single_seed")
    for point, (params, values) in by_point.items():
        seeds = [m["seed"] for m in member_rows if m["point"] == point]
        for key in values[0]:
            row = {"point": point, **params, "quantity": key}
            if single is not None:
                row["single"] = values[seeds.index(single)][key] if single in seeds else None
            rows.append({**row, **stats([v[key] for v in values], paper_value(paper, key, point))})
    return rows, member_rows, series


def paper_value(paper, key, point):
    """The paper's value of quantity `key` (`COLUMN@T`: of `COLUMN`) at `point`."""
    v = paper.get(key.split("@")[0].split("[")[0])
    return v.get(point) if isinstance(v, dict) else v


def rupture_table(spec, rows, member_rows):
    """Below the table of a `rupture` ensemble: per point the members that
    ruptured and when; varying one parameter, each seed's bracket."""
    out = []
    for r in rows:
        if r["quantity"] != "ruptured":
            continue
        t = next(q for q in rows if q["point"] == r["point"] and q["quantity"] == "t_rupture")
        out.append({
            "point": r["point"],
            "ruptured": f"{round(r['mean'] * r['n'])} of {r['n']}",
            "fraction": r["mean"],
            "t_rupture (ns), mean ± s.e.": f"{fmt(t['mean'])} ± {fmt(t['sem'])}",
            "t_rupture spread": f"{fmt(t['min'])} – {fmt(t['max'])}",
            "paper": fmt(r["paper"]),
        })
    text = "\nRupture (pore wider than one particle diameter, `workflow/scripts/rupture.py`):\n\n"
    text += markdown_table(list(out[0]), out)
    vary = list(spec.get("vary") or {})
    if len(vary) == 1:
        rows = brackets(member_rows, vary[0])
        text += f"\nEach seed's bracket of the critical `{vary[0]}`:\n\n"
        text += markdown_table(list(rows[0]), rows)
    return text


def fmt(v):
    """A number in a table: 4 significant digits; booleans as yes/no."""
    if v is None:
        return "—"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(fmt(r.get(h)) for h in header) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def table_md(spec, rows):
    """The summary table: per point and quantity, the `single_seed`
    member's value (when the ensemble names one: the single run it
    extends), mean ± standard error, n, spread, paper."""
    cells = [
        {
            "point": r["point"],
            "quantity": f"`{r['quantity']}`",
            **({f"seed {spec['single_seed']} alone": r["single"]} if "single" in r else {}),
            "mean ± standard error": f"{fmt(r['mean'])} ± {fmt(r['sem'])}",
            "n": r["n"] if not r["n_null"] else f"{r['n']} (+{r['n_null']} null)",
            "std": r["std"],
            "spread (min – max)": f"{fmt(r['min'])} – {fmt(r['max'])}",
            "paper": r["paper"],
            "paper inside spread": r["paper_inside"],
        }
        for r in rows
    ]
    return markdown_table(list(cells[0]), cells)


def write_csv(path, rows):
    header = list(dict.fromkeys(k for r in rows for k in r))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, header, lineterminator="\n")
        w.writeheader()
        w.writerows({k: ("" if r.get(k) is None else r.get(k)) for k in header} for r in rows)


def plot_quantities(path, name, rows, member_rows):
    """Each quantity against the points: every member (grey dot), the
    spread (grey bar), mean ± standard error (error bar), the paper's value
    (red cross); four panels a row."""
    quantities = list(dict.fromkeys(r["quantity"] for r in rows))
    ncols = min(4, len(quantities))
    nrows = -(-len(quantities) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.4 * ncols, 3.0 * nrows), squeeze=False)
    for ax in axes.flat[len(quantities):]:
        ax.set_visible(False)
    for ax, q in zip(axes.flat, quantities):
        sel = [r for r in rows if r["quantity"] == q and r["n"]]
        x = range(len(sel))
        for i, r in zip(x, sel):
            ys = [m[q] for m in member_rows if m["point"] == r["point"] and m[q] is not None]
            ax.plot([i + 0.15] * len(ys), ys, ".", color="0.45", ms=4, label="members" if i == 0 else None)
        ax.vlines(x, [r["min"] for r in sel], [r["max"] for r in sel], color="0.8", lw=8, label="spread")
        ax.errorbar(x, [r["mean"] for r in sel], yerr=[r["sem"] or 0 for r in sel], fmt="o", color="C0",
                    capsize=4, label="mean ± s.e.")
        px = [i for i, r in zip(x, sel) if r["paper"] is not None]
        if px:
            ax.plot(px, [sel[i]["paper"] for i in px], "x", color="C3", ms=9, mew=2, label="paper")
        ax.set_xticks(list(x), [r["point"] for r in sel], rotation=30, fontsize=8)
        ax.set_title(q, fontsize=9)
        ax.set_xlim(-0.6, len(sel) - 0.4)
    axes[0][0].legend(fontsize=7)
    fig.suptitle(name, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def common_steps(runs):
    """The steps every member's series has, in order."""
    steps = set(runs[0]["step"])
    for s in runs[1:]:
        steps &= set(s["step"])
    return sorted(steps)


def plot_series(path, name, spec, series):
    """Each series column against `t` per point: members (thin), the mean
    and its standard error (band), the paper's value (dashed)."""
    columns = spec.get("series", [])
    if not columns:
        raise ValueError(f"{name}: series: name at least one series.csv column to plot")
    paper = spec.get("paper") or {}
    fig, axes = plt.subplots(1, len(columns), figsize=(4.6 * len(columns), 3.4), squeeze=False)
    for ax, column in zip(axes[0], columns):
        for colour, (point, runs) in enumerate(series.items()):
            steps = common_steps(runs)
            index = [dict(zip(s["step"], range(len(s["step"])))) for s in runs]
            t = [runs[0]["t"][index[0][k]] for k in steps]
            at = [[s[column][i[k]] for k in steps] for s, i in zip(runs, index)]
            for y in at:
                ax.plot(t, [math.nan if v is None else v for v in y], color=f"C{colour}", lw=0.4, alpha=0.5)
            st = [stats(list(col)) for col in zip(*at)]
            mean = [math.nan if s["mean"] is None else s["mean"] for s in st]
            sem = [s["sem"] or 0.0 for s in st]
            ax.plot(t, mean, color=f"C{colour}", lw=1.6, label=f"{point} (n = {len(runs)})")
            ax.fill_between(t, [m - e for m, e in zip(mean, sem)], [m + e for m, e in zip(mean, sem)],
                            color=f"C{colour}", alpha=0.3)
        total = spec.get("free_energy") == "total"
        key = ("F_kBT_per_nm" if total else "F_per_particle_kBT_per_nm") if column == "F" else column
        if isinstance(paper.get(key), (int, float)):
            ax.axhline(paper[key], color="C3", ls="--", lw=1, label="paper")
        label_axes(ax, column, total)
    save_figure(fig, name, path)


def label_axes(ax, column, total):
    """A series plot's axis labels (`F` per particle in kBT/nm, or in total
    when `total`) and its legend."""
    ax.set_xlabel("t (ns)")
    unit = "(kBT/nm)" if total else "per particle (kBT/nm)"
    ax.set_ylabel(f"{column} {unit}" if column in FREE_ENERGY_COLUMNS else column)
    ax.legend(fontsize=7)


def save_figure(fig, name, path):
    """Titles the figure `name`, writes it to `path` and closes it."""
    fig.suptitle(name, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_report(name, spec, members, report):
    """Every file of the ensemble in the report folder `report`."""
    report = Path(report)
    (report / "img").mkdir(parents=True, exist_ok=True)
    rows, member_rows, series = aggregate(spec, members)
    write_csv(report / f"{name}.csv", rows)
    write_csv(report / f"{name}_members.csv", member_rows)
    table = table_md(spec, rows)
    if spec.get("rupture"):
        table += rupture_table(spec, rows, member_rows)
    (report / f"{name}_table.md").write_text(table)
    seeds = sorted({m["seed"] for m in members})
    head = list(member_rows[0])
    page = [
        f"# Ensemble `{name}`\n",
        f"{spec.get('description', '')}\n",
        f"Template `{spec['template']}`, fixed {spec.get('fixed') or {}}, seeds {seeds}, "
        f"{len(members)} runs. Written by the sweep workflow (`snakemake --cores 1`, README); "
        "do not edit by hand.\n",
        table,
        "Members:\n",
        markdown_table(head, member_rows),
        f"![{name}](img/{name}.png)\n",
        f"![{name}, series](img/{name}_series.png)\n",
    ]
    (report / f"{name}.md").write_text("\n".join(page))
    plot_quantities(report / "img" / f"{name}.png", name, rows, member_rows)
    plot_series(report / "img" / f"{name}_series.png", name, spec, series)


if "snakemake" in globals():
    sm = globals()["snakemake"]
    write_report(sm.wildcards.ensemble, sm.params.spec, sm.params.members, sm.params.report)
