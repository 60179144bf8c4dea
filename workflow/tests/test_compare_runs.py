"""`compare_runs.py` on two runs of the checked-in fixture (seeds 1 and 2 of
`fixture/rate0.05`, test_aggregate.py's module doc): the numbers expected
below are those files' own values read here with the csv and json modules
(the series row at t = 1 ns converted as `F / 10 / 4.114`), not with the
code under test."""

import csv
import json
import sys
from pathlib import Path

import pytest
import yaml

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE.parent / "scripts"))

import compare_runs  # noqa: E402

FIXTURE = HERE / "fixture" / "rate0.05"


def spec():
    return {
        "runs": {"seed 1": str(FIXTURE / "seed1"), "seed 2": str(FIXTURE / "seed2")},
        "quantities": ["S2_local", "closest_gap_min"],
        "series": ["F", "E"],
        "times": [1],
    }


def row_at(seed, t):
    with open(FIXTURE / f"seed{seed}" / "series.csv", newline="") as f:
        return next(r for r in csv.DictReader(f) if abs(float(r["t"]) - t) < 1e-9)


def test_a_comparison_tables_each_run_beside_the_other(tmp_path):
    config = tmp_path / "runs.yaml"
    config.write_text(yaml.safe_dump({"comparisons": {"pair": spec()}}))
    compare_runs.main([str(config), str(tmp_path / "report")])
    table = (tmp_path / "report" / "pair_table.md").read_text().splitlines()
    assert table[0] == "| quantity | seed 1 | seed 2 |"
    cells = {line.split(" | ")[0].strip("| `"): line.split(" | ")[1:] for line in table[2:]}
    assert list(cells) == ["S2_local", "closest_gap_min", "F@1", "E@1"]
    for column, seed in ((0, 1), (1, 2)):
        summary = json.loads((FIXTURE / f"seed{seed}" / "summary.json").read_text())
        row = row_at(seed, 1.0)
        assert float(cells["S2_local"][column].strip(" |")) == pytest.approx(summary["S2_local"], rel=1e-3)
        # F per particle in kBT/nm: 4 significant digits in the table.
        f = float(row["F"]) / 10 / 4.114
        assert float(cells["F@1"][column].strip(" |")) == pytest.approx(f, rel=1e-3)
        assert float(cells["E@1"][column].strip(" |")) == pytest.approx(float(row["E"]), rel=1e-3)
    assert (tmp_path / "report" / "img" / "pair_series.png").stat().st_size > 0


def test_a_missing_run_or_comparison_is_named_and_nothing_is_written(tmp_path):
    bad = spec()
    bad["runs"]["seed 9"] = str(tmp_path / "nowhere")
    config = tmp_path / "runs.yaml"
    config.write_text(yaml.safe_dump({"comparisons": {"pair": bad}}))
    with pytest.raises(SystemExit, match="seed 9.*nowhere/summary.json"):
        compare_runs.main([str(config), str(tmp_path / "report")])
    with pytest.raises(SystemExit, match="no comparison 'other'"):
        compare_runs.main([str(config), str(tmp_path / "report"), "other"])
    assert not (tmp_path / "report").exists()


def test_a_time_the_series_does_not_reach_is_an_error(tmp_path):
    late = spec()
    late["times"] = [500]
    with pytest.raises(ValueError, match="no row at t = 500"):
        compare_runs.compare(late)
