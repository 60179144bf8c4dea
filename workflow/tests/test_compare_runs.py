"""`compare_runs.py` on two runs of the checked-in fixture (seeds 1 and 2 of
`fixture/rate0.05`, test_aggregate.py's module doc): the numbers expected
below are those files' own values read here with the csv and json modules
(the series row at t = 1 ns converted as `F / 10 / 4.114`), not with the
code under test."""

import csv
import json
import shutil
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
    assert list(cells) == ["S2_local", "closest_gap_min", "F@1", "E@1", "t_last"]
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


def stopped_copy(tmp_path, rows, particles=None):
    """Seed 2's folder without its summary and cut to its first `rows`
    series rows (a run refused after them); with `particles`, a runner's
    first particle table of that many rows."""
    folder = tmp_path / "stopped"
    shutil.copytree(FIXTURE / "seed2", folder)
    (folder / "summary.json").unlink()
    lines = (folder / "series.csv").read_text().splitlines()
    (folder / "series.csv").write_text("\n".join(lines[: rows + 1]) + "\n")
    if particles is not None:
        (folder / "particles").mkdir()
        (folder / "particles" / "step_0000000.csv").write_text("i,x\n" + "0,0\n" * particles)
    return folder


def test_a_stopped_run_is_compared_at_the_times_it_reached(tmp_path):
    both = spec()
    both["times"] = [1, 2]
    both["runs"]["seed 2"] = str(stopped_copy(tmp_path, 2))
    both["stopped"] = ["seed 2"]
    rows, series = compare_runs.compare(both)
    cells = {r["quantity"].strip("`"): r for r in rows}
    assert [cells[k]["seed 2"] for k in ("S2_local", "closest_gap_min", "F@2", "E@2")] == [None] * 4
    row = row_at(2, 1.0)
    # F per particle in kBT/nm in the unit of seed 1's summary (10 particles)
    assert cells["F@1"]["seed 2"] == pytest.approx(float(row["F"]) / 10 / 4.114, rel=1e-3)
    assert cells["E@1"]["seed 2"] == pytest.approx(float(row["E"]), rel=1e-12)
    assert cells["t_last"]["seed 2"] == pytest.approx(1.0, abs=1e-12)
    assert cells["t_last"]["seed 1"] == pytest.approx(2.0, abs=1e-12)
    assert cells["F@2"]["seed 1"] is not None and len(series["seed 2"]["t"]) == 2
    # the plot's lines in the order of `runs`, as the table's columns
    assert list(series) == ["seed 1", "seed 2"]


def test_stopped_runs_are_checked(tmp_path):
    bad = spec()
    bad["stopped"] = ["seed 7"]
    with pytest.raises(ValueError, match=r"stopped: \['seed 7'\] are not among the runs"):
        compare_runs.compare(bad)
    bad["stopped"] = "seed 2"
    with pytest.raises(ValueError, match="stopped: give a list of run labels, not 'seed 2'"):
        compare_runs.compare(bad)
    bad["stopped"] = ["seed 1", "seed 2"]
    with pytest.raises(ValueError, match="at least one run must have finished"):
        compare_runs.compare(bad)
    # A run not listed as stopped still needs its summary.
    cut = spec()
    cut["runs"]["seed 2"] = str(stopped_copy(tmp_path, 2))
    with pytest.raises(ValueError, match="seed 2.*stopped/summary.json"):
        compare_runs.compare(cut)


def test_a_stopped_run_of_other_particles_is_refused(tmp_path):
    finished = tmp_path / "finished"
    shutil.copytree(FIXTURE / "seed1", finished)
    (finished / "particles").mkdir()
    (finished / "particles" / "step_0000000.csv").write_text("i,x\n" + "0,0\n" * 10)
    other = spec()
    other["runs"] = {"seed 1": str(finished), "seed 2": str(stopped_copy(tmp_path, 2, particles=12))}
    other["stopped"] = ["seed 2"]
    with pytest.raises(ValueError, match="12 particles, not the 10"):
        compare_runs.compare(other)
    (tmp_path / "stopped" / "particles" / "step_0000000.csv").write_text("i,x\n" + "0,0\n" * 10)
    assert compare_runs.compare(other)[0]
