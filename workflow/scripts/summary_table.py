"""The summary table of docs/reproduction.md from the ensembles' tables.

`config.yaml`'s `summary` is a list of lines, each `{line, ensemble, point,
quantity, paper}`: `line` names the result, `paper` gives the paper's
value in words (its number, when it has one, is the ensemble's own `paper`
for that quantity). For each line the table gives the paper's value, ours
from `REPORT/ENSEMBLE.csv` (written by `aggregate.py`) as mean ± standard
error with `n` (and the members without a finite value, `+k null`) and
the spread, and whether the paper's number lies in the
spread. A line whose ensemble, point or quantity is not in the report is
an error naming it.

The workflow's rule `summary` writes it to `REPORT/summary_table.md`,
spliced into the document between `<!-- ensemble summary -->` markers.
The same from the command line, without Snakemake's view of which runs
are missing: `summary_table.py CONFIG REPORT` (the `summary` of CONFIG).
"""

import csv
import sys
from pathlib import Path

import yaml


def number(text):
    return float(text) if text not in ("", None) else None


def fmt(v):
    return "—" if v is None else f"{v:.4g}"


def cell_row(line, report):
    """One line of the table from `REPORT/ENSEMBLE.csv`."""
    path = Path(report) / f"{line['ensemble']}.csv"
    if not path.exists():
        raise ValueError(f"summary line {line['line']!r}: no table {path} (run the workflow first)")
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["point"] == str(line["point"])
                and r["quantity"] == line["quantity"]]
    if len(rows) != 1:
        raise ValueError(f"summary line {line['line']!r}: {path} has no point {line['point']!r} "
                         f"with quantity {line['quantity']!r}")
    r = rows[0]
    mean, sem = number(r["mean"]), number(r["sem"])
    # members without a finite value (a `mu_asm` whose strain does not grow)
    # are counted beside n, as in the ensemble's own table
    nulls = int(r.get("n_null") or 0)
    n = r["n"] + (f" +{nulls} null" if nulls else "")
    inside = {"True": "yes", "False": "no"}.get(r["paper_inside"], "—")
    return {
        "result": line["line"],
        "paper": line.get("paper", fmt(number(r["paper"]))),
        "ours: mean ± s.e. (n)": f"{fmt(mean)} ± {fmt(sem)} ({n})",
        "spread (min – max)": f"{fmt(number(r['min']))} – {fmt(number(r['max']))}",
        "paper inside spread": inside,
        "ensemble": f"`{line['ensemble']}`",
    }


def table(lines, report):
    cells = [cell_row(line, report) for line in lines]
    header = list(cells[0])
    out = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    out += ["| " + " | ".join(c[h] for h in header) + " |" for c in cells]
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) != 2:
        sys.exit("usage: summary_table.py CONFIG REPORT")
    with open(argv[0]) as f:
        lines = yaml.safe_load(f)["summary"]
    try:
        text = table(lines, argv[1])
    except ValueError as e:
        sys.exit(f"{argv[0]}: {e}")
    (Path(argv[1]) / "summary_table.md").write_text(text)


if __name__ == "__main__":
    main(sys.argv[1:])
